int main() { return 0; } // bench_dem: lands with issue 4
