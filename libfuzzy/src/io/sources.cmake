# sources of the io stage (relative to libfuzzy/)
list(APPEND FUZZY_SOURCES src/io/io_util.cpp src/io/fcl_writer.cpp src/io/json.cpp src/io/fll.cpp src/io/fis.cpp
     src/io/load_any.cpp src/io/fcl_format.cpp)
