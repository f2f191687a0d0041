# Issue 6: [sweep] and [uncertainty] readers, the batch, and their reports.
target_sources(rockshed_io PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/study_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/study_batch.cpp
  ${CMAKE_CURRENT_LIST_DIR}/study_report.cpp)
