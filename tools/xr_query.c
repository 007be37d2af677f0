#include "xr_query.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bool ebt_xr_offers_extension(const char *name)
{
	uint32_t n = 0;
	if (XR_FAILED(xrEnumerateInstanceExtensionProperties(NULL, 0, &n, NULL)) || n == 0)
		return false;
	XrExtensionProperties *props = calloc(n, sizeof(*props));
	if (props == NULL)
		return false;
	for (uint32_t i = 0; i < n; i++)
		props[i].type = XR_TYPE_EXTENSION_PROPERTIES;
	bool found = false;
	if (XR_SUCCEEDED(xrEnumerateInstanceExtensionProperties(NULL, n, &n, props)))
		for (uint32_t i = 0; i < n && !found; i++)
			found = strcmp(props[i].extensionName, name) == 0;
	free(props);
	return found;
}

void ebt_xr_result_name(XrInstance instance, XrResult result, char name[XR_MAX_RESULT_STRING_SIZE])
{
	name[0] = '\0'; /* core validation strlen()s it before the call */
	if (instance == XR_NULL_HANDLE || XR_FAILED(xrResultToString(instance, result, name)))
		snprintf(name, XR_MAX_RESULT_STRING_SIZE, "%d", (int)result);
}
