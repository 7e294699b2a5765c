# Google Benchmark kernels (figures go into the closing notes, never into tests).
find_package(benchmark REQUIRED)
