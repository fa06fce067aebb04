// Linked into every executable of a sanitized build (UAVSIM_SANITIZE): the runtime options and
// the one suppression, in the binaries themselves, so that a test run by hand, by ctest or as a
// child of another test (cli_test runs uavsim) behaves the same without any environment.

extern "C" {

// Stop at the first report, with the whole stack; a report fails the test.
const char* __asan_default_options() {
  return "halt_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1:"
         "check_initialization_order=1:strict_init_order=1";
}

const char* __ubsan_default_options() { return "halt_on_error=1:print_stacktrace=1"; }

// Mesa's OSMesa (Debian 12, Mesa 22.3) keeps the framebuffer objects it makes in
// OSMesaMakeCurrent after OSMesaDestroyContext, which OsmesaContext calls: 480 bytes per
// process in five blocks, every stack inside libOSMesa. Only allocations made by OSMesa itself
// are suppressed; a leak of ours would still be reported.
const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

}  // extern "C"
