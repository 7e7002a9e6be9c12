# CPack packaging (filled by the foundation/viz work).
