# sources of the semantic stage (relative to libfuzzy/)
