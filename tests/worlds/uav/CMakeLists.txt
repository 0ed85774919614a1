# UAV world tests.
