# Owned by the viz/GUI work: the telltale desktop executable.
