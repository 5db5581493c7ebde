# The rule session has its own executable: it links CLIPS and other engine
# tests should not wait on it.
bifa_add_test(rule_session_test SOURCES rule_session_test.cpp DEPS bifa::engine)
