/* Loader negotiation and instance chaining, exactly per the loader
 * specification, against the built library (dlopen) and a mock next layer. */
#include <dlfcn.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "embody/XR_EMBODYX_avatar_pose.h"
#include "loader_negotiation.h"

#define LAYER_NAME "XR_APILAYER_NOVENDOR_embody"

static void *library;
static PFN_xrNegotiateLoaderApiLayerInterface negotiate;

typedef struct larger_loader_info {
	XrNegotiateLoaderInfo info;
	uint64_t future_field[4];
} larger_loader_info;

static XrNegotiateLoaderInfo good_loader_info(void)
{
	return (XrNegotiateLoaderInfo){
		.structType = XR_LOADER_INTERFACE_STRUCT_LOADER_INFO,
		.structVersion = XR_LOADER_INFO_STRUCT_VERSION,
		.structSize = sizeof(XrNegotiateLoaderInfo),
		.minInterfaceVersion = 1,
		.maxInterfaceVersion = XR_CURRENT_LOADER_API_LAYER_VERSION,
		.minApiVersion = XR_MAKE_VERSION(1, 0, 0),
		.maxApiVersion = XR_MAKE_VERSION(1, 0x3ff, 0xfff),
	};
}

static XrNegotiateApiLayerRequest good_request(void)
{
	return (XrNegotiateApiLayerRequest){
		.structType = XR_LOADER_INTERFACE_STRUCT_API_LAYER_REQUEST,
		.structVersion = XR_API_LAYER_INFO_STRUCT_VERSION,
		.structSize = sizeof(XrNegotiateApiLayerRequest),
	};
}

static void only_the_negotiation_function_is_exported(void **state)
{
	(void)state;
	assert_non_null(negotiate);
	const char *hidden[] = {"xrGetInstanceProcAddr", "xrCreateInstance", "xrCreateApiLayerInstance",
	                        "xrSyncActions", "ebl_xrGetInstanceProcAddr", "eb_avatar_create", "ebl_config_parse"};
	for (size_t i = 0; i < sizeof(hidden) / sizeof(hidden[0]); i++) {
		if (dlsym(library, hidden[i]))
			fail_msg("%s is visible from the layer library", hidden[i]);
	}
}

static void negotiation_fills_the_request(void **state)
{
	(void)state;
	XrNegotiateLoaderInfo info = good_loader_info();
	XrNegotiateApiLayerRequest request = good_request();
	assert_int_equal(negotiate(&info, LAYER_NAME, &request), XR_SUCCESS);
	assert_int_equal(request.layerInterfaceVersion, 1);
	assert_int_equal(XR_VERSION_MAJOR(request.layerApiVersion), 1);
	assert_int_equal(XR_VERSION_MINOR(request.layerApiVersion), 0);
	assert_non_null(request.getInstanceProcAddr);
	assert_non_null(request.createApiLayerInstance);

	PFN_xrVoidFunction self = NULL;
	assert_int_equal(request.getInstanceProcAddr(XR_NULL_HANDLE, "xrGetInstanceProcAddr", &self), XR_SUCCESS);
	assert_ptr_equal(self, (PFN_xrVoidFunction)request.getInstanceProcAddr);
}

static void newer_larger_structs_are_accepted(void **state)
{
	(void)state;
	larger_loader_info info = {.info = good_loader_info()};
	info.info.structVersion = XR_LOADER_INFO_STRUCT_VERSION + 1;
	info.info.structSize = sizeof(info);
	struct {
		XrNegotiateApiLayerRequest request;
		uint64_t future_field[4];
	} request = {.request = good_request()};
	request.request.structVersion = XR_API_LAYER_INFO_STRUCT_VERSION + 1;
	request.request.structSize = sizeof(request);
	assert_int_equal(negotiate(&info.info, LAYER_NAME, &request.request), XR_SUCCESS);
	assert_non_null(request.request.getInstanceProcAddr);
}

static void bad_structs_are_refused(void **state)
{
	(void)state;
	XrNegotiateLoaderInfo info;
	XrNegotiateApiLayerRequest request;

	info = good_loader_info(), request = good_request();
	info.structType = XR_LOADER_INTERFACE_STRUCT_API_LAYER_REQUEST;
	assert_int_equal(negotiate(&info, LAYER_NAME, &request), XR_ERROR_INITIALIZATION_FAILED);

	info = good_loader_info(), request = good_request();
	info.structSize = sizeof(info) - 8;
	assert_int_equal(negotiate(&info, LAYER_NAME, &request), XR_ERROR_INITIALIZATION_FAILED);

	info = good_loader_info(), request = good_request();
	info.structVersion = 0;
	assert_int_equal(negotiate(&info, LAYER_NAME, &request), XR_ERROR_INITIALIZATION_FAILED);

	info = good_loader_info(), request = good_request();
	request.structType = XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST;
	assert_int_equal(negotiate(&info, LAYER_NAME, &request), XR_ERROR_INITIALIZATION_FAILED);
	assert_null(request.getInstanceProcAddr);

	info = good_loader_info(), request = good_request();
	request.structSize = sizeof(request) - 8;
	assert_int_equal(negotiate(&info, LAYER_NAME, &request), XR_ERROR_INITIALIZATION_FAILED);

	info = good_loader_info();
	assert_int_equal(negotiate(&info, LAYER_NAME, NULL), XR_ERROR_INITIALIZATION_FAILED);
	request = good_request();
	assert_int_equal(negotiate(NULL, LAYER_NAME, &request), XR_ERROR_INITIALIZATION_FAILED);
}

static void version_ranges_must_contain_ours(void **state)
{
	(void)state;
	XrNegotiateLoaderInfo info;
	XrNegotiateApiLayerRequest request;

	info = good_loader_info(), request = good_request();
	info.minInterfaceVersion = 2, info.maxInterfaceVersion = 3;
	assert_int_equal(negotiate(&info, LAYER_NAME, &request), XR_ERROR_INITIALIZATION_FAILED);

	info = good_loader_info(), request = good_request();
	info.minInterfaceVersion = 0, info.maxInterfaceVersion = 0;
	assert_int_equal(negotiate(&info, LAYER_NAME, &request), XR_ERROR_INITIALIZATION_FAILED);

	info = good_loader_info(), request = good_request();
	info.minApiVersion = XR_MAKE_VERSION(1, 1, 0), info.maxApiVersion = XR_MAKE_VERSION(1, 1, 40);
	assert_int_equal(negotiate(&info, LAYER_NAME, &request), XR_ERROR_INITIALIZATION_FAILED);

	info = good_loader_info(), request = good_request();
	info.minApiVersion = XR_MAKE_VERSION(1, 0, 9), info.maxApiVersion = XR_MAKE_VERSION(1, 0, 9);
	assert_int_equal(negotiate(&info, LAYER_NAME, &request), XR_SUCCESS);

	info = good_loader_info(), request = good_request();
	assert_int_equal(negotiate(&info, "XR_APILAYER_OTHER_layer", &request), XR_ERROR_INITIALIZATION_FAILED);
}

/* ---- a mock next layer */

#define MOCK_INSTANCE ((XrInstance)(uintptr_t)0x5150)
static const XrApiLayerNextInfo *mock_seen_next_info;
static const char *mock_seen_extensions[8];
static uint32_t mock_seen_extension_count;
static const void *mock_seen_create_next;
static int mock_destroyed;

static XrResult XRAPI_CALL mock_destroy_instance(XrInstance instance)
{
	assert_ptr_equal(instance, MOCK_INSTANCE);
	mock_destroyed++;
	return XR_SUCCESS;
}

static XrResult XRAPI_CALL mock_gipa(XrInstance instance, const char *name, PFN_xrVoidFunction *function)
{
	(void)instance;
	if (strcmp(name, "xrDestroyInstance") == 0) {
		*function = (PFN_xrVoidFunction)mock_destroy_instance;
		return XR_SUCCESS;
	}
	*function = NULL;
	return XR_ERROR_FUNCTION_UNSUPPORTED;
}

static XrResult XRAPI_CALL mock_create(const XrInstanceCreateInfo *info, const XrApiLayerCreateInfo *layer_info,
                                       XrInstance *instance)
{
	mock_seen_next_info = layer_info->nextInfo;
	mock_seen_create_next = info->next;
	mock_seen_extension_count = info->enabledExtensionCount;
	for (uint32_t i = 0; i < info->enabledExtensionCount && i < 8; i++)
		mock_seen_extensions[i] = info->enabledExtensionNames[i];
	*instance = MOCK_INSTANCE;
	return XR_SUCCESS;
}

static void create_strips_our_extension_and_chains(void **state)
{
	(void)state;
	XrNegotiateLoaderInfo info = good_loader_info();
	XrNegotiateApiLayerRequest request = good_request();
	assert_int_equal(negotiate(&info, LAYER_NAME, &request), XR_SUCCESS);

	XrApiLayerNextInfo below = {.structType = XR_LOADER_INTERFACE_STRUCT_API_LAYER_NEXT_INFO,
	                            .structVersion = 1, .structSize = sizeof(below)};
	strcpy(below.layerName, "XR_APILAYER_BELOW_us");
	XrApiLayerNextInfo ours = {
		.structType = XR_LOADER_INTERFACE_STRUCT_API_LAYER_NEXT_INFO,
		.structVersion = XR_API_LAYER_NEXT_INFO_STRUCT_VERSION,
		.structSize = sizeof(ours),
		.nextGetInstanceProcAddr = mock_gipa,
		.nextCreateApiLayerInstance = mock_create,
		.next = &below,
	};
	strcpy(ours.layerName, LAYER_NAME);
	XrApiLayerCreateInfo layer_info = {
		.structType = XR_LOADER_INTERFACE_STRUCT_API_LAYER_CREATE_INFO,
		.structVersion = XR_API_LAYER_CREATE_INFO_STRUCT_VERSION,
		.structSize = sizeof(layer_info),
		.nextInfo = &ours,
	};
	const char *extensions[] = {"XR_KHR_convert_timespec_time", XR_EMBODYX_AVATAR_POSE_EXTENSION_NAME,
	                            "XR_EXT_debug_utils"};
	XrInstanceCreateInfo create = {.type = XR_TYPE_INSTANCE_CREATE_INFO,
	                               .enabledExtensionCount = 3,
	                               .enabledExtensionNames = extensions};
	strcpy(create.applicationInfo.applicationName, "test_negotiate");
	create.applicationInfo.apiVersion = XR_CURRENT_API_VERSION;
	XrInstance instance = XR_NULL_HANDLE;
	assert_int_equal(request.createApiLayerInstance(&create, &layer_info, &instance), XR_SUCCESS);
	assert_ptr_equal(instance, MOCK_INSTANCE);
	assert_ptr_equal(mock_seen_next_info, &below);
	assert_null(mock_seen_create_next);
	assert_int_equal(mock_seen_extension_count, 2);
	assert_string_equal(mock_seen_extensions[0], "XR_KHR_convert_timespec_time");
	assert_string_equal(mock_seen_extensions[1], "XR_EXT_debug_utils");
	/* the application's own array is untouched */
	assert_string_equal(extensions[1], XR_EMBODYX_AVATAR_POSE_EXTENSION_NAME);

	/* The next layer lacks most functions: the layer steps aside but still tears down. */
	PFN_xrDestroyInstance destroy = NULL;
	assert_int_equal(request.getInstanceProcAddr(instance, "xrDestroyInstance", (PFN_xrVoidFunction *)&destroy),
	                 XR_SUCCESS);
	assert_non_null(destroy);
	PFN_xrVoidFunction sync = NULL;
	assert_int_equal(request.getInstanceProcAddr(instance, "xrSyncActions", &sync), XR_ERROR_FUNCTION_UNSUPPORTED);
	assert_int_equal(destroy(instance), XR_SUCCESS);
	assert_int_equal(mock_destroyed, 1);

	/* A chain entry for another layer, or a malformed one, is refused. */
	strcpy(ours.layerName, "XR_APILAYER_SOMEONE_else");
	assert_int_equal(request.createApiLayerInstance(&create, &layer_info, &instance), XR_ERROR_INITIALIZATION_FAILED);
	strcpy(ours.layerName, LAYER_NAME);
	layer_info.structType = XR_LOADER_INTERFACE_STRUCT_API_LAYER_NEXT_INFO;
	assert_int_equal(request.createApiLayerInstance(&create, &layer_info, &instance), XR_ERROR_INITIALIZATION_FAILED);
	layer_info.structType = XR_LOADER_INTERFACE_STRUCT_API_LAYER_CREATE_INFO;
	ours.nextCreateApiLayerInstance = NULL;
	assert_int_equal(request.createApiLayerInstance(&create, &layer_info, &instance), XR_ERROR_INITIALIZATION_FAILED);
}

int main(int argc, char **argv)
{
	if (argc != 2) {
		fprintf(stderr, "usage: %s path/to/libXrApiLayer_embody.so\n", argv[0]);
		return 2;
	}
	library = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
	if (!library) {
		fprintf(stderr, "dlopen: %s\n", dlerror());
		return 1;
	}
	negotiate = (PFN_xrNegotiateLoaderApiLayerInterface)dlsym(library, "xrNegotiateLoaderApiLayerInterface");
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(only_the_negotiation_function_is_exported),
		cmocka_unit_test(negotiation_fills_the_request),
		cmocka_unit_test(newer_larger_structs_are_accepted),
		cmocka_unit_test(bad_structs_are_refused),
		cmocka_unit_test(version_ranges_must_contain_ours),
		cmocka_unit_test(create_strips_our_extension_and_chains),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
