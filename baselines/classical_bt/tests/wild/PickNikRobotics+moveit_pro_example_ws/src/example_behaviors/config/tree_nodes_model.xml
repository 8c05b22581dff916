<?xml version="1.0" encoding="utf-8" ?>
<root>
  <TreeNodesModel>
    <!-- Include additional SubTree metadata in this file. -->
  </TreeNodesModel>
</root>
