// Linked against every vtt:: target of the installed package (CMakeLists.txt): it only has to
// link and run.
int main() { return 0; }
