# Per-board constants (pin map, UART, sensor mode) and the composition of real drivers.
