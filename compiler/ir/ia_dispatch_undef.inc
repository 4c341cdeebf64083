// Ends a dispatch generated from Ops.def's interval column (see Ops.def):
// undefines OP and the IA_* macros that the dispatch defined.
#undef OP
#undef IA_NUM1
#undef IA_NUM2
#undef IA_NUM3
#undef IA_POWN
#undef IA_CMP
#undef IA_TRI1
#undef IA_TRI2
#undef IA_SELECT
#undef IA_LEAF
