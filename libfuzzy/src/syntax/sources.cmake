# sources of the syntax stage (relative to libfuzzy/)
