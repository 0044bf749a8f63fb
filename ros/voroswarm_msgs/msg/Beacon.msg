# What one drone tells its neighbours (voroswarm agent::Beacon). DDS type
# voroswarm_msgs::msg::dds_::Beacon_ on rt/uav<id>/beacon (reliable, keep last 10).
std_msgs/Header header               # stamp: when it was sent (simulated time in a world run); frame_id "world" (ENU)
uint64 step                          # the world's step it was sent at (exact time: step * time_step)
int32 sender_id
geometry_msgs/Point position         # the sender's own position estimate, z its altitude [m]
geometry_msgs/Vector3 velocity       # the horizontal velocity it last commanded itself [m/s]
geometry_msgs/Point virtual_agent    # in a cluster: its virtual agent as the sender last heard it [m]
float64 virtual_agent_stamp          # when the cluster's leader set it [s]; -inf: no news
geometry_msgs/Point seen_from        # with perception: where its camera was [m]
float64 seen_azimuth                 # [rad]
float64 seen_elevation               # [rad]
float64 seen_stamp                   # capture time [s]; -inf: no sighting
