add_executable(prismesh prismesh.cpp)
target_link_libraries(prismesh PRIVATE prismesh_plugins)
