add_executable(lid_driven_cavity 01-lid-driven-cavity/main.cpp)
target_link_libraries(lid_driven_cavity PRIVATE dfsi_dev)
add_executable(channel 02-channel/main.cpp)
target_link_libraries(channel PRIVATE dfsi_dev)
