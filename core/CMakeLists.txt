# One library per concern; dependencies point one way:
# common <- dem ; common <- rheology ; proto + dem <- scene ; scene + dem + rheology <- runner ;
# storage (SQLite) ; bus (ZeroMQ + proto) ; acquisition (parsers) <- clients, services ;
# scene + accuracy + twin + experiment <- campaign (never storage or bus);
# common <- morphology (liquid bridges and clusters, tomography volumes) <- runner.
set(MENISCUS_SKIP_LIBS "" CACHE STRING "core libraries to leave out of this build (development)")
foreach(lib common dem rheology scene accuracy morphology runner storage bus acquisition experiment twin campaign)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt AND NOT lib IN_LIST MENISCUS_SKIP_LIBS)
    add_subdirectory(${lib})
  endif()
endforeach()
