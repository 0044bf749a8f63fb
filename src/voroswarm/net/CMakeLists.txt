# The distributed runtime: the only module that knows DDS (Eclipse Cyclone DDS, Debian
# cyclonedds-dev; idlc from cyclonedds-tools turns msg/*.idl into C types and descriptors).
find_package(CycloneDDS REQUIRED)
find_package(OpenSSL REQUIRED)  # SHA-256 for ROS 2's type hashes
find_program(VOROSWARM_IDLC idlc REQUIRED)

set(idl_dir ${CMAKE_CURRENT_SOURCE_DIR}/msg)
set(idl_out ${CMAKE_CURRENT_BINARY_DIR}/msg)
set(idl_types builtin_interfaces/msg/Time std_msgs/msg/Header geometry_msgs/msg/Point geometry_msgs/msg/Vector3
              geometry_msgs/msg/Quaternion geometry_msgs/msg/Pose geometry_msgs/msg/PoseStamped
              voroswarm_msgs/msg/Beacon voroswarm_msgs/msg/Obstacle voroswarm_msgs/msg/Gaussian voroswarm_msgs/msg/DensityUpdate voroswarm_msgs/msg/Detection voroswarm_msgs/msg/AgentInput voroswarm_msgs/msg/SetPoint
              px4_msgs/msg/TrajectorySetpoint px4_msgs/msg/OffboardControlMode)
file(GLOB_RECURSE idl_files CONFIGURE_DEPENDS ${idl_dir}/*.idl)
set(idl_sources)
foreach(type ${idl_types})
  get_filename_component(folder ${type} DIRECTORY)
  # Plain CDR as ROS 2's Cyclone layer writes it: final types, no type information.
  add_custom_command(
    OUTPUT ${idl_out}/${type}.c ${idl_out}/${type}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${idl_out}/${folder}
    COMMAND ${VOROSWARM_IDLC} -t -x final -I ${idl_dir} -o ${idl_out}/${folder} ${idl_dir}/${type}.idl
    DEPENDS ${idl_files}
    COMMENT "idlc ${type}.idl")
  list(APPEND idl_sources ${idl_out}/${type}.c)
endforeach()
add_library(voroswarm_net_msgs STATIC ${idl_sources})
target_include_directories(voroswarm_net_msgs PUBLIC ${idl_out})
target_link_libraries(voroswarm_net_msgs PUBLIC CycloneDDS::ddsc)

voroswarm_module(net
  SOURCES dds.cpp messages.cpp agent_node.cpp dds_crew.cpp latency_histogram.cpp security.cpp type_hash.cpp px4_bridge.cpp
  DEPS voroswarm::sim voroswarm_net_msgs CycloneDDS::ddsc OpenSSL::Crypto
  TESTS test/net_test.cpp test/type_hash_test.cpp test/px4_bridge_test.cpp)
if(TARGET net_test)
  target_compile_definitions(net_test PRIVATE VOROSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
# Debian keeps the security plugins beside libddsc in a folder of their own.
find_file(VOROSWARM_DDS_SECURITY_AUTH libdds_security_auth.so PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian
          /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} NO_DEFAULT_PATH REQUIRED)
get_filename_component(dds_security_dir ${VOROSWARM_DDS_SECURITY_AUTH} DIRECTORY)
set_source_files_properties(security.cpp PROPERTIES COMPILE_DEFINITIONS VOROSWARM_DDS_SECURITY_DIR="${dds_security_dir}")
