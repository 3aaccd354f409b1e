# A consumer of the installed compiled parts: find_package(raykit COMPONENTS mesh scene image)
# must give raykit::mesh, raykit::scene and raykit::image with their private dependencies, so
# that this program links and runs.
cmake_minimum_required(VERSION 3.16)
project(raykit_consumer_libs LANGUAGES CXX)
find_package(raykit 0.1 CONFIG REQUIRED COMPONENTS mesh scene image)
add_executable(consumer consumer_libs.cpp)
target_link_libraries(consumer PRIVATE raykit::scene raykit::mesh raykit::image)
