# fineplan::uncertainty — the sources of uncertainty of the thesis's chapter 3
# and their compositions (position discs and angle bounds, normal-direction
# bounds, the force cube Ug, the velocity cone).
file(GLOB UNCERTAINTY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
fineplan_library(uncertainty SOURCES ${UNCERTAINTY_SOURCES} DEPS fineplan::cspace)
# CGAL 5.5.1's arrangements downcast face handles in a way UBSan's vptr check
# rejects (see tests/slice_oracle_test.cpp); the one translation unit that
# instantiates them is built without that check in the sanitizer build.
if(FINEPLAN_SANITIZE)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cell_region.cpp PROPERTIES
                              COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
