# Validation tests: the real applications on real case folders (label validation).
