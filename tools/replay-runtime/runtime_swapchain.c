/* Swapchains: a headless session has none. The functions exist because the
 * loader dispatches every core function; they answer as the specification
 * requires when there is nothing to render to. */
#include "runtime.h"

static XrResult enumerate_formats(XrSession session, uint32_t capacity, uint32_t *out_count,
                                  int64_t *formats)
{
	if (ebr_session_get(session) == NULL)
		return XR_ERROR_HANDLE_INVALID;
	bool fill;
	return ebr_two_call(capacity, out_count, formats, 0, &fill);
}

static XrResult XRAPI_CALL ebr_xrEnumerateSwapchainFormats(XrSession session,
                                                           uint32_t formatCapacityInput,
                                                           uint32_t *formatCountOutput,
                                                           int64_t *formats)
{
	EBR_LOCKED(enumerate_formats(session, formatCapacityInput, formatCountOutput, formats));
}

static XrResult create_swapchain(XrSession session, const XrSwapchainCreateInfo *info,
                                 XrSwapchain *out_swapchain)
{
	if (ebr_session_get(session) == NULL)
		return XR_ERROR_HANDLE_INVALID;
	EBR_CHECK_TYPE(info, XR_TYPE_SWAPCHAIN_CREATE_INFO);
	if (out_swapchain == NULL)
		return XR_ERROR_VALIDATION_FAILURE;
	/* no format is supported (xrEnumerateSwapchainFormats lists none) */
	return XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED;
}

static XrResult XRAPI_CALL ebr_xrCreateSwapchain(XrSession session,
                                                 const XrSwapchainCreateInfo *createInfo,
                                                 XrSwapchain *swapchain)
{
	EBR_LOCKED(create_swapchain(session, createInfo, swapchain));
}

/* No swapchain handle is ever valid. */
static XrResult XRAPI_CALL ebr_xrDestroySwapchain(XrSwapchain swapchain)
{
	(void)swapchain;
	return XR_ERROR_HANDLE_INVALID;
}

static XrResult XRAPI_CALL ebr_xrEnumerateSwapchainImages(XrSwapchain swapchain,
                                                          uint32_t imageCapacityInput,
                                                          uint32_t *imageCountOutput,
                                                          XrSwapchainImageBaseHeader *images)
{
	(void)swapchain;
	(void)imageCapacityInput;
	(void)imageCountOutput;
	(void)images;
	return XR_ERROR_HANDLE_INVALID;
}

static XrResult XRAPI_CALL ebr_xrAcquireSwapchainImage(XrSwapchain swapchain,
                                                       const XrSwapchainImageAcquireInfo *info,
                                                       uint32_t *index)
{
	(void)swapchain;
	(void)info;
	(void)index;
	return XR_ERROR_HANDLE_INVALID;
}

static XrResult XRAPI_CALL ebr_xrWaitSwapchainImage(XrSwapchain swapchain,
                                                    const XrSwapchainImageWaitInfo *info)
{
	(void)swapchain;
	(void)info;
	return XR_ERROR_HANDLE_INVALID;
}

static XrResult XRAPI_CALL ebr_xrReleaseSwapchainImage(XrSwapchain swapchain,
                                                       const XrSwapchainImageReleaseInfo *info)
{
	(void)swapchain;
	(void)info;
	return XR_ERROR_HANDLE_INVALID;
}

const ebr_proc ebr_swapchain_procs[] = {
	EBR_PROC(xrEnumerateSwapchainFormats),
	EBR_PROC(xrCreateSwapchain),
	EBR_PROC(xrDestroySwapchain),
	EBR_PROC(xrEnumerateSwapchainImages),
	EBR_PROC(xrAcquireSwapchainImage),
	EBR_PROC(xrWaitSwapchainImage),
	EBR_PROC(xrReleaseSwapchainImage),
	EBR_PROC_END,
};
