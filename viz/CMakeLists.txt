# VTK pipelines and the Qt 6 bridge widget (filled by the viz work).
