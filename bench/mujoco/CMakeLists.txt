# bench/mujoco: the exported cat (felis export --mjcf) in MuJoCo, side by side with Bullet
# (docs/performance.md, "MuJoCo side by side"). Built only where MuJoCo's headers and library are
# found (Debian: libmujoco-dev, scripts/setup.sh); felis itself and its other tests never need it.
# We look for the files, not for MuJoCo's CMake package (Debian's needs libqhull-dev to generate).
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(NOT EXISTS "${MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h" OR NOT MUJOCO_LIBRARY)
  message(STATUS "felis: MuJoCo not found (libmujoco-dev): skipping bench/mujoco_compare and "
                 "the MuJoCo drop test")
  return()
endif()
message(STATUS "felis: MuJoCo found (${MUJOCO_LIBRARY}): building bench/mujoco_compare and "
               "the MuJoCo drop test")

felis_library(felis_mujoco_cat SOURCES mujoco_cat.cpp DEPS felis_body)
target_include_directories(felis_mujoco_cat SYSTEM PUBLIC ${MUJOCO_INCLUDE_DIR})
target_link_libraries(felis_mujoco_cat PUBLIC ${MUJOCO_LIBRARY})

# Run: build/bench/mujoco_compare configs/walk.yaml
add_executable(mujoco_compare mujoco_compare.cpp)
target_compile_options(mujoco_compare PRIVATE ${FELIS_WARNINGS})
target_link_libraries(mujoco_compare PRIVATE felis_mujoco_cat felis_scenarios CLI11::CLI11)
set_target_properties(mujoco_compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

felis_test(mujoco_cat_test SOURCES mujoco_cat_test.cpp DEPS felis_mujoco_cat felis_scenarios)
