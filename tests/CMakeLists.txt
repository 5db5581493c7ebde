add_subdirectory(geometry)
add_subdirectory(corpus)
add_subdirectory(engine)
add_subdirectory(project)
