# fineplan::io — what fineplan reads and writes: the task file's YAML reader
# (INTERFACE §1), the JSON of INTERFACE §3-4, the SVG pictures, G-Nom as DOT,
# the tables. It sits after the domain modules (kernel <- cspace <-
# uncertainty <- states <- io <- apps): nothing in them includes io/, a serializer or
# yaml-cpp (docs/decisions/0012).
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The viewer's page (io/viewer/page.html) compiled in, as the default task is.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/viewer/page.html FINEPLAN_VIEW_PAGE)
configure_file(view_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/view_page.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/viewer/page.html)
fineplan_library(io SOURCES ${IO_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/view_page.cpp DEPS fineplan::planner nlohmann_json::nlohmann_json)
# yaml-cpp only behind io/task_yaml.cpp (the reader); tests that read
# expectation files link it themselves.
target_link_libraries(fineplan_io PRIVATE yaml-cpp)
