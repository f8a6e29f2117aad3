flotilla_add_test(kb_tests
  SOURCES knowledge_base_test.cpp merge_property_test.cpp codec_test.cpp snapshot_test.cpp concurrency_test.cpp
          deletion_test.cpp csv_test.cpp
  LIBS flotilla_kb flotilla_test_support)
