# sources of the compile stage (relative to libfuzzy/)
