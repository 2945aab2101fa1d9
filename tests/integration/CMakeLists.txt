# Each area registers its own unit test executable in a CMakeLists of its own folder.
meniscus_add_subdirectories()
