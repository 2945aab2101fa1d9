meniscus_add_test(NAME storage_tests LABEL unit
  SOURCES schema_test.cpp transaction_test.cpp job_store_test.cpp writer_test.cpp twin_store_test.cpp
    accuracy_model_store_test.cpp
    campaign_store_test.cpp
    calibration_store_test.cpp
    run_store_test.cpp
    key_store_test.cpp
    tomography_store_test.cpp
  LIBS meniscus::storage)
