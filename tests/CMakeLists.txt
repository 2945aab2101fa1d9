# The test executables are declared with meniscus_add_test (cmake/MeniscusTargets.cmake).
foreach(area unit integration validation hard slurm browser)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
