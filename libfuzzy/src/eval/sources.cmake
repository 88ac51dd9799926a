# sources of the eval stage (relative to libfuzzy/)
