# engine/body: the only folder that includes Bullet. We use Bullet's double-precision build
# (libBullet*-float64; every file including Bullet headers needs BT_USE_DOUBLE_PRECISION).
# CMake's FindBullet finds the float build and Bullet's own CONFIG file is broken, so we name the
# libraries directly.
find_path(BULLET_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)
foreach(lib BulletDynamics BulletCollision LinearMath)
  find_library(BULLET64_${lib} ${lib}-float64 REQUIRED)
  list(APPEND BULLET64_LIBRARIES ${BULLET64_${lib}})
endforeach()

felis_library(felis_body SOURCES model_spec.cpp passive_torques.cpp cat_body.cpp mjcf_export.cpp)
target_include_directories(felis_body SYSTEM PRIVATE ${BULLET_INCLUDE_DIR})
target_compile_definitions(felis_body PRIVATE BT_USE_DOUBLE_PRECISION)
target_link_libraries(felis_body PRIVATE ${BULLET64_LIBRARIES})

felis_test(body_test SOURCES cat_body_test.cpp mjcf_export_test.cpp DEPS felis_body)
