# A robot profile with a misspelt key.
max_sped: 0.3
