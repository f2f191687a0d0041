# [sweep] and [uncertainty] readers, the batch and the study reports.
target_sources(test_io PRIVATE ${CMAKE_CURRENT_LIST_DIR}/test_study_reader.cpp)
