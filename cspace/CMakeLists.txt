# fineplan::cspace — basic contacts, C-surfaces, classification, slices, the
# topology over orientation, written once over the arithmetic (the float build
# finds polynomial roots with Eigen's companion-matrix solver, arithmetic.cpp).
file(GLOB CSPACE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
fineplan_library(cspace SOURCES ${CSPACE_SOURCES} DEPS fineplan::kernel)
target_link_libraries(fineplan_cspace PRIVATE Eigen3::Eigen)
