# The generated pages and the committed tables (label `docs`):
#  docs_generated_current     every generated block of docs/reproduction.md,
#                             docs/time-step-audit.md and docs/performance.md equals what
#                             scripts/generate_reports.py prints from the committed tables,
#                             campaigns, `orowan claims` and `orowan plan`
#  docs_committed_tables_parse  every CSV under bench/results/ reads with Python's csv module and
#                             pandas with the header's field count on every row
add_test(NAME docs_generated_current
         COMMAND ${OROWAN_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/generate_reports.py --check
                 --orowan $<TARGET_FILE:orowan>)
add_test(NAME docs_committed_tables_parse
         COMMAND ${OROWAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/committed_tables_test.py
                 ${PROJECT_SOURCE_DIR}/bench/results)
set_tests_properties(docs_generated_current docs_committed_tables_parse PROPERTIES LABELS docs)
