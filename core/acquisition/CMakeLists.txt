# Parsers of rheometer exports and a follower for a file that is still being written.
# Knows no protobuf, ZeroMQ or SQLite: the daemon and the CLI wrap it.
meniscus_add_library(meniscus_acquisition ALIAS meniscus::acquisition
  INCLUDE include PRIVATE_INCLUDE src
  SOURCES
    src/annular_channels.cpp
    src/assembler.cpp
    src/channels.cpp
    src/column_mapping.cpp
    src/detect.cpp
    src/follower.cpp
    src/model.cpp
    src/number_style.cpp
    src/parse.cpp
    src/parse_error.cpp
    src/pipeline.cpp
    src/units.cpp
    src/formats/generic_csv.cpp
    src/formats/header_gap.cpp
    src/formats/labelled_columns.cpp
    src/formats/reader.cpp
    src/formats/rheocompass.cpp
    src/formats/rheoplus.cpp
    src/formats/rspace.cpp
    src/formats/trios.cpp
    src/text/byte_decoder.cpp
    src/text/cells.cpp
    src/text/line_splitter.cpp
  # iconv is part of glibc: no extra library to link.
  PUBLIC meniscus::common
  PRIVATE spdlog::spdlog)
