# Unit tests: one suite per core folder, no processes, no devices.
