# The rule session has its own executable: it links CLIPS and other engine
# tests should not wait on it.
bifa_add_test(rule_session_test SOURCES rule_session_test.cpp DEPS bifa::engine)

# Phase 1, the attribute set and the traces format; reads the corpus.
bifa_add_test(phase1_test SOURCES phase1_test.cpp DEPS bifa::engine bifa::corpus)
