# What a drone asks of its flight stack until its next tick, on rt/uav<id>/set_point.
# DDS type voroswarm_msgs::msg::dds_::SetPoint_.
uint8 PHASE_TAKEOFF=0
uint8 PHASE_COVERAGE=1
uint8 PHASE_LANDING=2
uint8 PHASE_HEMISPHERE=3             # covering the hemisphere around an object
std_msgs/Header header
uint64 step                          # the step of the input it answers
uint8 phase
geometry_msgs/Vector3 velocity       # velocity reference, world ENU [m/s]
float64 altitude                     # the mission altitude held [m]
bool hold_heading                    # true: keep the current heading, yaw unused
float64 yaw                          # about z from the world x axis [rad]
