# What a drone's host (the world, or a flight stack's bridge) gives its software on
# rt/uav<id>/input, and what it asks of it now. DDS type voroswarm_msgs::msg::dds_::AgentInput_.
uint8 REQUEST_NONE=0                 # take the beacons and the measurement, answer nothing
uint8 REQUEST_BEACON=1               # then answer with a Beacon on rt/uav<id>/beacon
uint8 REQUEST_SET_POINT=2            # then tick and answer with a SetPoint on rt/uav<id>/set_point
uint8 REQUEST_END=3                  # the run is over
std_msgs/Header header
uint64 step
Beacon[] beacons                     # heard since the last input, in the order they arrived (before the measurement)
bool has_measurement
geometry_msgs/Pose measurement       # the drone's own state estimate: GNSS x, y, altimeter z [m], attitude body FLU to world ENU
Obstacle[] obstacles                 # with a measurement: the obstacles its sensors report now (kept until the next report)
DensityUpdate[] density_updates      # the ground station's updates heard since the last input, in order (the last one holds)
Detection[] detections               # with perception and a measurement: the boxes found in the image taken with it
uint8 request
