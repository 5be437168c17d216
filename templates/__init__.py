"""jinja2 templates of every generated file that is not maths (installed as codegen.templates)."""
