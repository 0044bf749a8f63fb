#pragma once
// The C types idlc generates from the IDL files beside this header (into the build tree): each
// struct with its topic descriptor, e.g. voroswarm_msgs_msg_dds__Beacon_ and
// voroswarm_msgs_msg_dds__Beacon__desc, DDS type name "voroswarm_msgs::msg::dds_::Beacon_".
#include "geometry_msgs/msg/PoseStamped.h"
#include "voroswarm_msgs/msg/AgentInput.h"
#include "voroswarm_msgs/msg/Beacon.h"
#include "voroswarm_msgs/msg/SetPoint.h"
#include "px4_msgs/msg/OffboardControlMode.h"
#include "px4_msgs/msg/TrajectorySetpoint.h"
