from typing import Any, Optional

COLUMNS: tuple[str, ...]

def symmetrize(gdf: Any, *, geographic: Optional[bool] = ..., **opts: Any) -> Any: ...
