find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
exoservo_add_module(report
  SOURCES src/cartesian_panels.cpp src/comparison.cpp src/html_report.cpp src/log_csv.cpp src/metrics.cpp src/metrics_json.cpp src/output_files.cpp src/svg_plot.cpp
  PUBLIC_DEPS exoservo::control
  PRIVATE_DEPS nlohmann_json::nlohmann_json fmt::fmt)
