# The store's schema: group and dataset names, status codes, string widths. Header-only; the
# engine writes by it, the reducer and `orowan status` read by it.
add_library(orowan_store_schema INTERFACE)
target_include_directories(orowan_store_schema INTERFACE ${PROJECT_SOURCE_DIR})

# Whether a file is an orowan store at all (store_identity.hpp): shared by the engine, which
# opens stores, and the reducer, so neither gives store advice about a file that is not one.
add_library(orowan_store_identity store_identity.cpp)
target_link_libraries(orowan_store_identity PUBLIC orowan_store_schema orowan_hdf5
                      PRIVATE orowan_options)
