// The public extension header compiles as C++ and its structs are usable there.
#include <embody/XR_EMBODYX_avatar_pose.h>

#include <cstdio>

int main()
{
	XrAvatarJointLocationEMBODYX joints[XR_AVATAR_JOINT_COUNT_EMBODYX] = {};
	XrAvatarJointLocationsEMBODYX locations{};
	locations.type = XR_TYPE_AVATAR_JOINT_LOCATIONS_EMBODYX;
	locations.jointCount = XR_AVATAR_JOINT_COUNT_EMBODYX;
	locations.jointLocations = joints;
	PFN_xrLocateAvatarJointsEMBODYX locate = nullptr;
	XrEventDataAvatarCalibrationChangedEMBODYX event{};
	static_assert(sizeof(event) <= sizeof(XrEventDataBuffer), "event fits the buffer");
	std::printf("%d %p\n", static_cast<int>(locations.jointCount), reinterpret_cast<void *>(locate));
	return locations.jointCount == 14 ? 0 : 1;
}
