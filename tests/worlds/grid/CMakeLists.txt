# Grid world tests.
