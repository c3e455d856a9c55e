# A project outside dfsi that finds the installed package, as a user's code would.
cmake_minimum_required(VERSION 3.16)
project(dfsi_consumer LANGUAGES CXX)
set(DFSI_COMPONENTS "cholmod" CACHE STRING "components to request")
find_package(dfsi CONFIG REQUIRED COMPONENTS ${DFSI_COMPONENTS})
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE dfsi::dfsi dfsi::cholmod)
