# fineplan::kernel — exact numbers, orientations, certified rounding,
# algebraic numbers, the interval filter, the task's data and the refusals
# that need only its polygons, names and tolerances (task_validate). The YAML
# reader is io/task_yaml: yaml-cpp is not linked here.
file(GLOB KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The embedded default task: examples/block_corner.yaml compiled in.
file(READ ${PROJECT_SOURCE_DIR}/examples/block_corner.yaml FINEPLAN_DEFAULT_TASK)
configure_file(default_task.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_task.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/examples/block_corner.yaml)

# backend/ (CGAL's intervals behind fineplan's names) is compiled in here.
fineplan_library(kernel
  SOURCES ${KERNEL_SOURCES} ${PROJECT_SOURCE_DIR}/backend/interval.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/default_task.cpp
  DEPS CGAL::CGAL PkgConfig::GMPXX PkgConfig::MPFR)
