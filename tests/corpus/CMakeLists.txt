bifa_add_test(corpus_test SOURCES corpus_test.cpp DEPS bifa::corpus)
