# Modules from the bottom layer up; each links only what sits below it (docs/architecture.md).
laserslam_module(common DEPS Eigen3::Eigen)
laserslam_module(geometry DEPS laserslam_common Eigen3::Eigen)
laserslam_module(sensors DEPS laserslam_geometry)
laserslam_module(io DEPS laserslam_sensors yaml-cpp nlohmann_json::nlohmann_json PNG::PNG ZLIB::ZLIB
                 BZip2::BZip2 PkgConfig::LZ4 PkgConfig::ZSTD PkgConfig::SQLITE3)
laserslam_module(sim DEPS laserslam_io laserslam_sensors)
laserslam_module(devices DEPS laserslam_io laserslam_sensors Threads::Threads)
laserslam_module(eval DEPS laserslam_io laserslam_geometry)
laserslam_module(grid DEPS laserslam_io laserslam_sensors)
laserslam_module(matching DEPS laserslam_grid TBB::tbb)
laserslam_module(landmarks DEPS laserslam_sensors)
laserslam_module(perception DEPS laserslam_grid)
# The run report: plain data in, one self-contained HTML page out (front end in report/web/).
laserslam_module(report DEPS laserslam_grid laserslam_io OpenSSL::Crypto)
include(${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake)
laserslam_embed_files(laserslam_report HEADER laserslam/report/report_assets.h
                      ENTRIES kReportScript report/web/report.js kReportStyle report/web/report.css)
laserslam_module(slam DEPS laserslam_matching laserslam_landmarks TBB::tbb)
laserslam_module(navigation DEPS laserslam_grid)
# The pipelines layer, one module per system (each folder's README.md says what it wires).
laserslam_module(pipelines/outputs DEPS laserslam_slam laserslam_report laserslam_eval)
laserslam_module(pipelines/logs DEPS laserslam_io)
laserslam_module(pipelines/slam DEPS laserslam_pipelines_outputs)
laserslam_module(pipelines/live DEPS laserslam_pipelines_slam laserslam_devices laserslam_sim)
laserslam_module(pipelines/helmet DEPS laserslam_pipelines_live laserslam_perception)
laserslam_module(pipelines/helmet_experiment DEPS laserslam_pipelines_helmet)
laserslam_module(pipelines/lawn DEPS laserslam_pipelines_outputs laserslam_perception
                 laserslam_sim)
laserslam_module(pipelines/wheelchair DEPS laserslam_pipelines_live laserslam_navigation)
# HTTP for `view` and `--serve` (cpp-httplib from Debian): serves reports and live runs.
laserslam_module(web DEPS laserslam_report laserslam_common PkgConfig::HTTPLIB Threads::Threads)

# Everything, for the CLI, tests and benchmarks.
add_library(laserslam INTERFACE)
target_link_libraries(laserslam INTERFACE laserslam_pipelines_helmet_experiment laserslam_pipelines_lawn
                                          laserslam_pipelines_wheelchair laserslam_pipelines_logs
                                          laserslam_web)
