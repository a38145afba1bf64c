# doc/CASES.md's settings tables are generated from the settings tables of the code
# (spheruleSettings): this fails when the document differs, printing the command that
# regenerates it (label doc, part of the default ./Alltest).
add_test(NAME docCasesSettings COMMAND spheruleSettings -check ${PROJECT_SOURCE_DIR}/doc/CASES.md)
set_tests_properties(docCasesSettings PROPERTIES LABELS doc)
