# A plugin written outside this repository, as an integrator would: find the installed SDK, add one plugin.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<where grasp is installed> && cmake --build build
#   GRASP_PLUGIN_PATH=$PWD/build grasp plugins list
cmake_minimum_required(VERSION 3.22)
project(top_down_scorer VERSION 1.0.0 LANGUAGES CXX)

find_package(GraspPlanner 0.1 REQUIRED)
grasp_add_plugin(top_down_scorer SOURCES top_down_scorer.cpp)
