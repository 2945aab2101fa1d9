meniscus_add_test(NAME accuracy_choice_tests LABEL unit
  SOURCES choose_test.cpp
  LIBS meniscus::accuracy meniscus::scene meniscus::common)
