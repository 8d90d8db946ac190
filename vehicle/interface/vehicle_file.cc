#include "vehicle/interface/vehicle_file.h"

namespace lagr {

const SettingsFile& VehicleFile() {
  static const SettingsFile file(
      "vehicle file (vehicle/lagr.yaml)",
      {{"body", "the body: vehicle/model/vehicle_config.h (its geometry: vehicle/interface/robot_description.h)"},
       {"drive", "the drive: vehicle/model/vehicle_config.h (its geometry: vehicle/interface/robot_description.h)"},
       {"sensors", "rate and noise of each sensor: vehicle/model/sensor_config.h (the IR mounts: "
                   "vehicle/interface/robot_description.h)"},
       {"pose_filter", "the pose filter: perception/pose/pose_filter.h"},
       {"cameras", "the stereo camera rig: vehicle/model/camera_rig_config.h"},
       {"perception", "the learner and stereo: perception/learner/perception_options.h, "
                      "perception/stereo/stereo_options.h"},
       {"calibration", "the onboard software's belief about the robot minus the truth: "
                       "vehicle/interface/robot_description.h"}});
  return file;
}

}  // namespace lagr
