/* The replay runtime without the loader: the negotiation contract of the
 * loader specification, the one exported symbol, and a whole session run
 * (which the sanitizer build checks for leaks with nothing suppressed).
 * test_replay_runtime_direct RUNTIME.so */
#include <dlfcn.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "loader_negotiation.h"
#include "make_trace.h"

static const char *runtime_path;
static void *library;
static PFN_xrNegotiateLoaderRuntimeInterface negotiate;
static PFN_xrGetInstanceProcAddr gipa;
static char trace_path[] = "/tmp/embody_test_direct_XXXXXX";

#define XR_OK(call) assert_int_equal((call), XR_SUCCESS)

static XrNegotiateLoaderInfo loader_info(void)
{
	XrNegotiateLoaderInfo info = {
		.structType = XR_LOADER_INTERFACE_STRUCT_LOADER_INFO,
		.structVersion = XR_LOADER_INFO_STRUCT_VERSION,
		.structSize = sizeof(XrNegotiateLoaderInfo),
		.minInterfaceVersion = 1,
		.maxInterfaceVersion = XR_CURRENT_LOADER_RUNTIME_VERSION,
		.minApiVersion = XR_MAKE_VERSION(1, 0, 0),
		.maxApiVersion = XR_MAKE_VERSION(1, 0x3ff, 0xfff),
	};
	return info;
}

static XrNegotiateRuntimeRequest runtime_request(void)
{
	XrNegotiateRuntimeRequest r = {
		.structType = XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST,
		.structVersion = XR_RUNTIME_INFO_STRUCT_VERSION,
		.structSize = sizeof(XrNegotiateRuntimeRequest),
	};
	return r;
}

static int setup(void **state)
{
	(void)state;
	if (!make_trace_replayed(trace_path, 30, 90.0, NULL))
		return -1;
	library = dlopen(runtime_path, RTLD_NOW | RTLD_LOCAL);
	if (library == NULL) {
		fprintf(stderr, "%s\n", dlerror());
		return -1;
	}
	negotiate = (PFN_xrNegotiateLoaderRuntimeInterface)dlsym(library,
	                                                         "xrNegotiateLoaderRuntimeInterface");
	return negotiate != NULL ? 0 : -1;
}

static int teardown(void **state)
{
	(void)state;
	make_trace_remove(trace_path, NULL);
	dlclose(library);
	return 0;
}

static void test_only_the_negotiation_function_is_exported(void **state)
{
	(void)state;
	assert_non_null(negotiate);
	assert_null(dlsym(library, "xrGetInstanceProcAddr"));
	assert_null(dlsym(library, "xrCreateInstance"));
	assert_null(dlsym(library, "ebt_trace_parse"));
	assert_null(dlsym(library, "eb_joint_name"));
	assert_null(dlsym(library, "ebr_lock"));
}

static void test_negotiation_follows_the_loader_specification(void **state)
{
	(void)state;
	XrNegotiateLoaderInfo info = loader_info();
	XrNegotiateRuntimeRequest req = runtime_request();
	XR_OK(negotiate(&info, &req));
	assert_int_equal(req.runtimeInterfaceVersion, 1);
	assert_int_equal(XR_VERSION_MAJOR(req.runtimeApiVersion), 1);
	assert_int_equal(XR_VERSION_MINOR(req.runtimeApiVersion), 0);
	assert_non_null(req.getInstanceProcAddr);
	gipa = req.getInstanceProcAddr;

	info.structType = XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST;
	assert_int_equal(negotiate(&info, &req), XR_ERROR_INITIALIZATION_FAILED);
	info = loader_info();
	info.structSize = sizeof(info) - 4;
	assert_int_equal(negotiate(&info, &req), XR_ERROR_INITIALIZATION_FAILED);
	info = loader_info();
	info.minInterfaceVersion = info.maxInterfaceVersion = 2;
	assert_int_equal(negotiate(&info, &req), XR_ERROR_INITIALIZATION_FAILED);
	info = loader_info();
	info.minApiVersion = XR_MAKE_VERSION(1, 1, 0);
	assert_int_equal(negotiate(&info, &req), XR_ERROR_INITIALIZATION_FAILED);
	info = loader_info();
	req.structVersion = 7;
	assert_int_equal(negotiate(&info, &req), XR_ERROR_INITIALIZATION_FAILED);
	assert_int_equal(negotiate(NULL, &req), XR_ERROR_INITIALIZATION_FAILED);
}

#define GET(name)                                                                          \
	PFN_##name name = NULL;                                                            \
	XR_OK(gipa(instance, #name, (PFN_xrVoidFunction *)&name))

static void test_a_whole_session(void **state)
{
	(void)state;
	assert_non_null(gipa);
	XrInstance instance = XR_NULL_HANDLE;
	PFN_xrVoidFunction f;
	assert_int_equal(gipa(XR_NULL_HANDLE, "xrDestroyInstance", &f), XR_ERROR_HANDLE_INVALID);
	assert_int_equal(gipa((XrInstance)(uintptr_t)42, "xrDestroyInstance", &f),
	                 XR_ERROR_HANDLE_INVALID);
	GET(xrCreateInstance);
	const char *ext = XR_MND_HEADLESS_EXTENSION_NAME;
	XrInstanceCreateInfo ci = {.type = XR_TYPE_INSTANCE_CREATE_INFO,
	                           .applicationInfo = {.applicationName = "direct",
	                                               .apiVersion = XR_MAKE_VERSION(1, 0, 0)},
	                           .enabledExtensionCount = 1,
	                           .enabledExtensionNames = &ext};
	ci.applicationInfo.apiVersion = XR_MAKE_VERSION(2, 0, 0);
	assert_int_equal(xrCreateInstance(&ci, &instance), XR_ERROR_API_VERSION_UNSUPPORTED);
	ci.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
	XR_OK(xrCreateInstance(&ci, &instance));
	assert_int_equal(gipa(instance, "xrNoSuchFunction", &f), XR_ERROR_FUNCTION_UNSUPPORTED);
	GET(xrGetSystem);
	GET(xrCreateSession);
	GET(xrBeginSession);
	GET(xrPollEvent);
	GET(xrWaitFrame);
	GET(xrBeginFrame);
	GET(xrEndFrame);
	GET(xrCreateReferenceSpace);
	GET(xrLocateSpace);
	GET(xrCreateActionSet);
	GET(xrCreateAction);
	GET(xrStringToPath);
	GET(xrSuggestInteractionProfileBindings);
	GET(xrAttachSessionActionSets);
	GET(xrSyncActions);
	GET(xrCreateActionSpace);
	GET(xrDestroyInstance);
	GET(xrCreateSwapchain);

	XrSystemGetInfo sg = {.type = XR_TYPE_SYSTEM_GET_INFO,
	                      .formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY};
	XrSystemId system;
	XR_OK(xrGetSystem(instance, &sg, &system));
	XrSessionCreateInfo sci = {.type = XR_TYPE_SESSION_CREATE_INFO, .systemId = system};
	XrSession session;
	XR_OK(xrCreateSession(instance, &sci, &session));
	XrSession second;
	assert_int_equal(xrCreateSession(instance, &sci, &second), XR_ERROR_LIMIT_REACHED);
	XrSwapchainCreateInfo swci = {.type = XR_TYPE_SWAPCHAIN_CREATE_INFO};
	XrSwapchain sw;
	assert_int_equal(xrCreateSwapchain(session, &swci, &sw), XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED);
	XrActionSetCreateInfo asi = {.type = XR_TYPE_ACTION_SET_CREATE_INFO,
	                             .actionSetName = "direct",
	                             .localizedActionSetName = "direct"};
	XrActionSet set;
	XR_OK(xrCreateActionSet(instance, &asi, &set));
	XrActionCreateInfo aci = {.type = XR_TYPE_ACTION_CREATE_INFO,
	                          .actionType = XR_ACTION_TYPE_POSE_INPUT,
	                          .actionName = "grip",
	                          .localizedActionName = "grip"};
	XrAction grip;
	XR_OK(xrCreateAction(set, &aci, &grip));
	XrPath profile, binding;
	XR_OK(xrStringToPath(instance, "/interaction_profiles/khr/simple_controller", &profile));
	XR_OK(xrStringToPath(instance, "/user/hand/left/input/grip/pose", &binding));
	XrActionSuggestedBinding b = {grip, binding};
	XrInteractionProfileSuggestedBinding sb = {
		.type = XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING,
		.interactionProfile = profile,
		.countSuggestedBindings = 1,
		.suggestedBindings = &b};
	XR_OK(xrSuggestInteractionProfileBindings(instance, &sb));
	XR_OK(xrSuggestInteractionProfileBindings(instance, &sb)); /* replaces, no leak */
	XrSessionActionSetsAttachInfo ai = {.type = XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO,
	                                    .countActionSets = 1,
	                                    .actionSets = &set};
	XR_OK(xrAttachSessionActionSets(session, &ai));
	XrReferenceSpaceCreateInfo rci = {.type = XR_TYPE_REFERENCE_SPACE_CREATE_INFO,
	                                  .referenceSpaceType = XR_REFERENCE_SPACE_TYPE_STAGE,
	                                  .poseInReferenceSpace = {.orientation = {0, 0, 0, 1}}};
	XrSpace stage, hand;
	XR_OK(xrCreateReferenceSpace(session, &rci, &stage));
	XrActionSpaceCreateInfo sci2 = {.type = XR_TYPE_ACTION_SPACE_CREATE_INFO,
	                                .action = grip,
	                                .poseInActionSpace = {.orientation = {0, 0, 0, 1}}};
	XR_OK(xrCreateActionSpace(session, &sci2, &hand));
	XrEventDataBuffer e = {.type = XR_TYPE_EVENT_DATA_BUFFER};
	while (xrPollEvent(instance, &e) == XR_SUCCESS)
		e.type = XR_TYPE_EVENT_DATA_BUFFER;
	XrSessionBeginInfo bi = {.type = XR_TYPE_SESSION_BEGIN_INFO,
	                         .primaryViewConfigurationType =
	                             XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO};
	XR_OK(xrBeginSession(session, &bi));
	XrActiveActionSet active = {set, XR_NULL_PATH};
	XrActionsSyncInfo sync = {.type = XR_TYPE_ACTIONS_SYNC_INFO,
	                          .countActiveActionSets = 1,
	                          .activeActionSets = &active};
	for (int i = 0; i < 40; i++) {
		XrFrameState fs = {.type = XR_TYPE_FRAME_STATE};
		XR_OK(xrWaitFrame(session, NULL, &fs));
		XR_OK(xrBeginFrame(session, NULL));
		XR_OK(xrSyncActions(session, &sync));
		XrSpaceLocation loc = {.type = XR_TYPE_SPACE_LOCATION};
		XR_OK(xrLocateSpace(hand, stage, fs.predictedDisplayTime, &loc));
		assert_int_equal(loc.locationFlags, 15);
		XrFrameEndInfo end = {.type = XR_TYPE_FRAME_END_INFO,
		                      .displayTime = fs.predictedDisplayTime,
		                      .environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE};
		XR_OK(xrEndFrame(session, &end));
	}
	/* destroying the instance while the session runs frees everything */
	XR_OK(xrDestroyInstance(instance));
	assert_int_equal(xrDestroyInstance(instance), XR_ERROR_HANDLE_INVALID);
}

int main(int argc, char **argv)
{
	if (argc != 2) {
		fprintf(stderr, "usage: test_replay_runtime_direct RUNTIME.so\n");
		return 2;
	}
	runtime_path = argv[1];
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_only_the_negotiation_function_is_exported),
		cmocka_unit_test(test_negotiation_follows_the_loader_specification),
		cmocka_unit_test(test_a_whole_session),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
