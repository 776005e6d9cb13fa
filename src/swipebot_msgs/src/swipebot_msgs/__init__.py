"""SwipeBot's shared contract: messages (generated) and the semantic classes loader."""
