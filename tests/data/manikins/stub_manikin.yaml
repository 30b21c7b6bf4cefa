# Stands in for a manikin file in the study loader's tests, which only check
# that the path resolves and exists; the manikin file format is read elsewhere.
