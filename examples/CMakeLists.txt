# One executable per case folder: dfsi_example(<target> <folder>/main.cpp); named command-line
# options by CLI11 (header only).
find_package(CLI11 CONFIG REQUIRED)
function(dfsi_example name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE dfsi_dev CLI11::CLI11)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # interface_method.hpp
endfunction()

dfsi_example(lid_driven_cavity 01-lid-driven-cavity/main.cpp)
dfsi_example(channel 02-channel/main.cpp)
dfsi_example(taylor_green 03-taylor-green/main.cpp)
dfsi_example(cylinder 04-cylinder/main.cpp)
dfsi_example(settling_disk 05-settling-disk/main.cpp)
dfsi_example(rotating_ellipse 06-rotating-ellipse/main.cpp)
dfsi_example(sphere 07-sphere/main.cpp)
dfsi_example(oscillating_cylinder 08-oscillating-cylinder/main.cpp)
dfsi_example(disk_in_channel 09-disk-in-channel/main.cpp)
dfsi_example(settling_sphere 10-settling-sphere/main.cpp)
dfsi_example(ellipsoid_in_channel 11-ellipsoid-in-channel/main.cpp)
