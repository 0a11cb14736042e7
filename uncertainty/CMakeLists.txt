# fineplan::uncertainty — the sources of uncertainty of the thesis's chapter 3
# and their compositions (position discs and angle bounds, normal-direction
# bounds, the force cube Ug, the velocity cone).
file(GLOB UNCERTAINTY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
fineplan_library(uncertainty SOURCES ${UNCERTAINTY_SOURCES} DEPS fineplan::cspace)
