# The study workflow (workflows/study/, docs/study.md): its tiny sweep through Snakemake on this
# machine, one job failing on purpose, and its report from the tracked kept results alone. The same
# sweep through a single-node Slurm is run by CI:
#   bash tests/scripts/study_sweep.sh --slurm <build>/examples <work dir>
# No .cpp files here: tests/CMakeLists.txt makes a test executable of every folder that has some.
if(TARGET biaxial AND TARGET localization AND TARGET envelope AND TARGET mh_properties)
  add_test(NAME study.tiny_sweep_local
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/study_sweep.sh $<TARGET_FILE_DIR:biaxial>
            ${CMAKE_CURRENT_BINARY_DIR}/tiny_sweep_local)
  # Snakemake runs two biaxial jobs at a time.
  set_tests_properties(study.tiny_sweep_local PROPERTIES LABELS study PROCESSORS 2 TIMEOUT 900)
endif()
if(TARGET mh_properties)
  # A fresh results folder regenerates the report from the tracked kept results alone (no run).
  add_test(NAME study.report_from_kept_results
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/study_from_kept.sh $<TARGET_FILE_DIR:mh_properties>
            ${CMAKE_CURRENT_BINARY_DIR}/from_kept)
  set_tests_properties(study.report_from_kept_results PROPERTIES LABELS study TIMEOUT 300)
endif()
# Parts of the report on hand-made inputs: spec section 10 read off one run, stopped against failed
# jobs (Python only, quick).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME study.report_parts
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/scripts/study_report_parts.py)
  set_tests_properties(study.report_parts PROPERTIES LABELS report TIMEOUT 60)
endif()
