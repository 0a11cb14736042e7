# fineplan::planner — chapter 6 (DESIGN §8, STATES.md P0-P10): the task
# model DG-Nom, the final states and the search for a complete contingent
# plan over what can be observed, with its certificate and its check.
file(GLOB PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
fineplan_library(planner SOURCES ${PLANNER_SOURCES} DEPS fineplan::states)
