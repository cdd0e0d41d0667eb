# A program of its own using the installed VariPlan core:
#   cmake -S examples/consumer -B consumer-build -DCMAKE_PREFIX_PATH=<VariPlan's install prefix>
cmake_minimum_required(VERSION 3.25)
project(VariPlanConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(VariPlan 0.1 CONFIG REQUIRED)
add_executable(solve_and_plan solve_and_plan.cpp)
target_link_libraries(solve_and_plan PRIVATE VariPlan::core)
