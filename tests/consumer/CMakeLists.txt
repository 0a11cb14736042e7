# A project outside fineplan's tree that uses its installed CMake package
# (tools/test.sh: `cmake --install build/release --prefix build/install`, then
# this project configured with -DCMAKE_PREFIX_PATH=build/install).
cmake_minimum_required(VERSION 3.25)
project(fineplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(fineplan 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fineplan::io)
