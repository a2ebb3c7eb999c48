# the malformed-input corpus (helper E)
