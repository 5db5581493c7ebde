# A program that embeds Bifa through its C API, built against an installed
# Bifa (cmake --install): docs/embedding.md.
#   cmake -S examples/embed -B build-example -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(bifa_embed_example LANGUAGES C)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
find_package(Bifa 0.1 REQUIRED)
add_executable(bifa-embed-example embed_example.c)
target_link_libraries(bifa-embed-example PRIVATE Bifa::embed)
