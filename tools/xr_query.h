/* What an OpenXR application asks the loader before and beside its calls:
 * whether the runtime (with the enabled layers) offers an instance
 * extension, and a result's name for a message. */
#ifndef EMBODY_TOOLS_XR_QUERY_H
#define EMBODY_TOOLS_XR_QUERY_H

#include <stdbool.h>

#include <openxr/openxr.h>

/* False too when the list cannot be read. */
bool ebt_xr_offers_extension(const char *name);
/* The result's name from xrResultToString, or its number without an instance
 * or when the runtime cannot name it. */
void ebt_xr_result_name(XrInstance instance, XrResult result, char name[XR_MAX_RESULT_STRING_SIZE]);

#endif
