# A disc a drone's sensors report (voroswarm agent::Obstacle), in an AgentInput.
geometry_msgs/Point center           # world ENU, z unused [m]
float64 radius                       # [m]
