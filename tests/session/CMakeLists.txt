# The workbench's Qt-free session: refresh (compile, validate, style, render)
# and the rule gallery, with a differential test against CLIPS.
bifa_add_test(edit_session_test SOURCES edit_session_test.cpp gallery_test.cpp labelling_test.cpp DEPS bifa::workbench_session)
