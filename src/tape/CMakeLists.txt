# tape stage: the compiled instruction tape and the evaluators that walk it.
add_library(imp_tape
  tape.cpp
  simplify.cpp
  simplification_cache.cpp
  scalar_evaluators.cpp
  branch_jet_evaluator.cpp
  common_direction.cpp
  batch_evaluator.cpp
  batch_gradient_evaluator.cpp
  batch_jet_evaluator.cpp
)
target_include_directories(imp_tape PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(imp_tape PUBLIC imp_field glm::glm)
# errno is never read, and setting it keeps GCC from vectorising sqrt in the batch
# evaluator's lane loops; results are unchanged.
target_compile_options(imp_tape PRIVATE -fno-math-errno)
# Nothing reads floating-point exception flags either; without this GCC will not turn
# the selects of lane_math.hpp into packed blends (it may not speculate an arm that
# could raise a flag), and the transcendental lane loops stay scalar. Values unchanged.
set_source_files_properties(batch_evaluator.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
# The derivative evaluators' lane loops read and write several rows of one slot, which
# GCC cannot prove apart; -O2's very cheap cost model will not add the one runtime
# overlap check per loop that vectorising them needs, the dynamic one does.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(batch_gradient_evaluator.cpp batch_jet_evaluator.cpp
    PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fvect-cost-model=dynamic")
else()
  set_source_files_properties(batch_gradient_evaluator.cpp batch_jet_evaluator.cpp
    PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
endif()
