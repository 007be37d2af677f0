#include "dispatch.h"

#include <string.h>

#include "log.h"

bool ebl_dispatch_init(ebl_dispatch *dispatch, PFN_xrGetInstanceProcAddr gipa, XrInstance instance)
{
	memset(dispatch, 0, sizeof(*dispatch));
	dispatch->GetInstanceProcAddr = gipa;
	bool complete = true;
#define EBL_DISPATCH_RESOLVE(name) \
	if (XR_FAILED(gipa(instance, "xr" #name, (PFN_xrVoidFunction *)&dispatch->name)) || !dispatch->name) { \
		dispatch->name = NULL; \
		EBL_ERROR("the next layer or runtime has no xr" #name "; avatar disabled"); \
		complete = false; \
	}
	EBL_NEXT_FUNCTIONS(EBL_DISPATCH_RESOLVE)
#undef EBL_DISPATCH_RESOLVE
	return complete;
}
