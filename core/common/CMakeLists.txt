# The vocabulary shared by every library: constants, error types, the formulas of the control
# numbers and the bridge, the file formats every output uses (CSV records, whole-file atomic
# writes) and user text made safe to print. Standard library and POSIX only, so that core/dem may
# depend on it.
meniscus_add_library(meniscus_common STATIC ALIAS meniscus::common INCLUDE include
  SOURCES src/csv_writer.cpp src/atomic_file.cpp src/printable.cpp)
