# The example built against an installed loadhq:
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-example
cmake_minimum_required(VERSION 3.18)
project(loadhq_example LANGUAGES C)
find_package(loadhq 0.1 REQUIRED)
add_executable(steady_turn steady_turn.c)
target_link_libraries(steady_turn PRIVATE loadhq::loadhq)
