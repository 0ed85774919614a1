# Install/consumer test is added with the install work.
