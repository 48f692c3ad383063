# The OWL API (Debian's libowlapi-java) is what Protégé loads files with: when it and a JDK are
# installed, check that Experiment One's files, and a trained Jackal model's, load with every
# rule intact (`external` tests).
find_program(FAULTBENCH_JAVAC javac)
if(FAULTBENCH_EXTERNAL_TESTS AND FAULTBENCH_JAVAC AND EXISTS /usr/share/java/owlapi-distribution.jar)
  add_test(NAME experiments.GlassFilesLoadInTheOwlApi
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_glass_files.sh $<TARGET_FILE:faultbench>
      ${FAULTBENCH_ROOT}/ml/data/glass.arff ${CMAKE_CURRENT_BINARY_DIR}/owlapi_check)
  add_test(NAME diagnosis.JackalModelFilesLoadInTheOwlApi
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_jackal_model.sh $<TARGET_FILE:faultbench>
      ${FAULTBENCH_ROOT}/scenarios ${CMAKE_CURRENT_BINARY_DIR}/owlapi_jackal_check)
  set_tests_properties(experiments.GlassFilesLoadInTheOwlApi diagnosis.JackalModelFilesLoadInTheOwlApi
                       PROPERTIES LABELS external)
endif()
