add_library(csg_driver STATIC driver.cpp)
target_link_libraries(csg_driver PUBLIC csg_lower csg_passes csg_ir csg_sema csg_frontend PRIVATE csg_defaults)
