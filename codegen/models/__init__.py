"""The paper's equations, written once as CasADi expressions.

Each module holds one part of the paper and says which equations it implements.
The functions take and return CasADi SX expressions (or plain floats) so that the
same law is used for symbolic analysis, code generation and simulation.
"""
