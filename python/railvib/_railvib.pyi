# see __init__.pyi
