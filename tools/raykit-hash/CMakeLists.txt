# raykit-hash: a fingerprint of every method's results over the oracle families and raw random
# inputs (both precisions), to prove that a refactor changed no result bit. It uses the public
# API only, so the same source builds against any revision of the headers.
add_executable(raykit-hash raykit_hash.cpp)
target_include_directories(raykit-hash PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(raykit-hash PRIVATE raykit::raykit raykit::oracle)
