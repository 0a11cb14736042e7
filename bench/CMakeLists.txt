# Google Benchmark programs (added with cspace)
