# Recorded sessions: the exoservo.dataset/1 format, its streaming writer and validating reader
# (datasets/README.md). Below control: the loop never sees it; apps adapts the loop's records.
find_package(Boost 1.66 REQUIRED)
find_package(Threads REQUIRED)
exoservo_add_module(datasets
  SOURCES src/csv.cpp src/format.cpp src/meta.cpp src/reader.cpp src/writer.cpp
  PUBLIC_DEPS exoservo::core exoservo::vision
  PRIVATE_DEPS yaml-cpp Boost::headers Threads::Threads)
