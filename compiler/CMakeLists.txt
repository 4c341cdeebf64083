# The compiler libraries, bottom up. Each directory defines one library.
add_subdirectory(support)   # csg_support: InternalError
add_subdirectory(frontend)  # csg_frontend: source, diag, lexer, parser, loader, sema
add_subdirectory(ir)        # csg_ir: ops, builder, printer, parser, verifier, interpreter
add_subdirectory(eval)      # csg_eval: the interval tape VM and TapeField
add_subdirectory(passes)    # csg_passes: one pass per file + the pipeline
add_subdirectory(sema)      # csg_sema: names and types
add_subdirectory(lower)     # csg_lower: AST -> IR
add_subdirectory(vm)        # csg_vm: .vm files -> IR
add_subdirectory(driver)    # csg_driver: file -> optimized IR, used by tools
add_subdirectory(backend)   # csg_backend_glsl (and later C++): IR -> source
add_subdirectory(kernel_build)  # csg_kernel_build: kernel source -> .so/.o/.a, cached
