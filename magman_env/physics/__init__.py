"""Physics of the MagMan platform: constants and the vectorised coil model (SPEC sections 1-3)."""
