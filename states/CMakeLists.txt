# fineplan::states — the states of the task (thesis chapter 5, STATES.md):
# forces and friction in C3, polyhedral cones, the reaction, realization and
# observation domains of every state.
file(GLOB STATES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
fineplan_library(states SOURCES ${STATES_SOURCES} DEPS fineplan::uncertainty)
