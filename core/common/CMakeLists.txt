# Small header-only vocabulary shared by every library: constants, error types.
meniscus_add_library(meniscus_common INTERFACE ALIAS meniscus::common INCLUDE include)
