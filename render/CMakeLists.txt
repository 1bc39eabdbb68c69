# render: the only layer that includes GL. OSMesa off-screen rendering, PNG, ffmpeg video,
# gnuplot figures. Inputs: engine/body/body_state.hpp (header-only) and CSV files.

felis_library(felis_render
  SOURCES
    bitmap_font.cpp
    camera.cpp
    csv_header.cpp
    gnuplot_script.cpp
    plots.cpp
    png_reader.cpp
    png_writer.cpp
    primitive_mesh.cpp
    scene_maths.cpp
    scene_renderer.cpp
    snapshot_strip.cpp
    subprocess.cpp
    video_writer.cpp
  DEPS felis_common Eigen3::Eigen PkgConfig::OSMESA PNG::PNG)

felis_test(felis_render_scene_test
  SOURCES scene_renderer_test.cpp scene_maths_test.cpp camera_test.cpp DEPS felis_render)
felis_test(felis_render_image_io_test SOURCES png_writer_test.cpp snapshot_strip_test.cpp
  DEPS felis_render)
felis_test(felis_render_video_test SOURCES video_writer_test.cpp DEPS felis_render)
felis_test(felis_render_plots_test SOURCES plots_test.cpp DEPS felis_render)

# Reports ms/frame for rendering, PNG writing and video encoding (no thresholds).
add_executable(felis_render_speed render_speed.cpp)
target_compile_options(felis_render_speed PRIVATE ${FELIS_WARNINGS})
target_link_libraries(felis_render_speed PRIVATE felis_render)
