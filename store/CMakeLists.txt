# The store's schema: group and dataset names, status codes, string widths. Header-only; the
# engine writes by it, the reducer and `orowan status` read by it.
add_library(orowan_store_schema INTERFACE)
target_include_directories(orowan_store_schema INTERFACE ${PROJECT_SOURCE_DIR})
