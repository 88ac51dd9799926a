# sources of the io stage (relative to libfuzzy/)
