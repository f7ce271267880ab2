add_executable(prismesh prismesh.cpp huge_pages.cpp)
target_link_libraries(prismesh PRIVATE prismesh_plugins)
