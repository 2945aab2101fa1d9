# The dashboard's page (meniscusd --http): index.html, app.js and style.css of this folder, and
# uPlot from npm as package-lock.json pins it (npm ci into the build folder; the registry only at
# build time, never when the page is served), built into a library meniscusd links.
# playwright-core comes with it for the browser tests (tests/browser).
find_program(MENISCUS_NPM npm)
if(NOT MENISCUS_NPM)
  message(FATAL_ERROR "npm not found: run deploy/install-deps.sh (the dashboard's uPlot comes from npm)")
endif()

set(modules ${CMAKE_CURRENT_BINARY_DIR}/node_modules)
set(MENISCUS_DASHBOARD_NODE_MODULES ${modules} CACHE INTERNAL "node_modules of the dashboard")
# npm dates the files it unpacks in 1985, so a stamp tells when it last ran.
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/npm-ci.stamp
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/package.json
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${CMAKE_CURRENT_BINARY_DIR}
  COMMAND ${MENISCUS_NPM} ci --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/npm-ci.stamp
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DEPENDS package.json package-lock.json
  COMMENT "npm ci: uPlot and playwright-core as package-lock.json pins them")
add_custom_target(dashboard_node_modules DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/npm-ci.stamp)

set(page_files index.html app.js style.css)
set(assets "")
foreach(file ${page_files})
  list(APPEND assets "/${file}=${CMAKE_CURRENT_SOURCE_DIR}/${file}")
endforeach()
list(APPEND assets "/uPlot.iife.min.js=${modules}/uplot/dist/uPlot.iife.min.js"
                   "/uPlot.min.css=${modules}/uplot/dist/uPlot.min.css")
list(JOIN assets "|" assets)  # a ';' would split the command line
set(generated ${CMAKE_CURRENT_BINARY_DIR}/dashboard_assets.cpp)
add_custom_command(OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${generated} "-DASSETS=${assets}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS embed_assets.cmake ${page_files} ${CMAKE_CURRENT_BINARY_DIR}/npm-ci.stamp
  COMMENT "Embedding the dashboard's files"
  VERBATIM)

meniscus_add_library(meniscus_dashboard_assets STATIC ALIAS meniscus::dashboard_assets
  INCLUDE include
  SOURCES ${generated})
