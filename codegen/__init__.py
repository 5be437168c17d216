"""marc-codegen: ARC / MARC hydraulic active-suspension force controllers written once
in CasADi, generated as C99, and verified in closed loop through a cffi binding."""

__version__ = "0.1.0"
