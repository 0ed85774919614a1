# Layer 4: command-line programs.
