# The store's schema table (label `store`): docs/store.md holds exactly the dataset tables
# generated from store/store_schema.hpp (`store_schema_doc --write docs/store.md` updates it).
add_executable(store_schema_doc store_schema_doc.cpp)
target_link_libraries(store_schema_doc PRIVATE orowan_store_schema spdlog::spdlog)
add_test(NAME store_schema_doc_current
         COMMAND store_schema_doc --check ${PROJECT_SOURCE_DIR}/docs/store.md)
set_tests_properties(store_schema_doc_current PROPERTIES LABELS "store;engine")
