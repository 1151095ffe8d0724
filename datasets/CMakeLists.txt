# Recorded sessions: the exoservo.dataset/1 format, its streaming writer and validating reader
# (datasets/README.md). Below control: the loop never sees it; apps adapts the loop's records.
find_package(Boost 1.66 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
exoservo_add_module(datasets
  SOURCES src/add_truth.cpp src/csv.cpp src/extracted_files.cpp src/format.cpp src/meta.cpp src/reader.cpp src/writer.cpp
  PUBLIC_DEPS exoservo::core exoservo::vision
  PRIVATE_DEPS yaml-cpp fmt::fmt Boost::headers Threads::Threads)
