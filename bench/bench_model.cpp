int main() { return 0; } // bench_model: lands with issue 2
