# fineplan::io — what fineplan reads and writes beyond the task file: the
# JSON of INTERFACE §3-4, the SVG pictures, G-Nom as DOT, the tables. It sits
# after the domain modules (kernel <- cspace <- uncertainty <- io <- apps):
# nothing in them includes io/ or a serializer (docs/decisions/0012).
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
fineplan_library(io SOURCES ${IO_SOURCES} DEPS fineplan::uncertainty nlohmann_json::nlohmann_json)
