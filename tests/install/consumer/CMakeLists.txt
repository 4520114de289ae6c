# A program outside drpack's tree that uses the installed library through find_package(drpack)
# (scripts/dev/install_check.sh builds it against a fresh install).
cmake_minimum_required(VERSION 3.20)
project(drpack_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(drpack 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE drpack::drpack)
