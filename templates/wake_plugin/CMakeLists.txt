# A rotorlab wake plugin built out of tree against an installed rotorlab (docs/writing_a_plugin.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<rotorlab prefix> && cmake --build build
#   ROTORLAB_PLUGIN_PATH=$PWD/build rotorlab plugins
cmake_minimum_required(VERSION 3.18)
project(wake_constant LANGUAGES CXX)
find_package(rotorlab 0.1 REQUIRED)
rotorlab_add_plugin(wake_constant register.cpp)
