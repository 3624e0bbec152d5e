<ServerManagerConfiguration>
  <!-- DECPLYReader (vtkDECPLYReader). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="sources">
    <SourceProxy name="DECPLYReader"
                 class="vtkDECPLYReader"
                 label="DEC PLY Reader">
      <Documentation long_help="Read Stanford PLY meshes (.ply, ASCII or binary), triangle strips (tristrips elements) included, with a parser that refuses malformed files instead of crashing."
                     short_help="Read PLY meshes, strips included.">
        Reads Stanford PLY files (format ascii, binary_little_endian or
        binary_big_endian 1.0) with a parser of its own, following the header:
        elements may come in any order and unknown ones (such as the camera of
        a MeshLab range map) are skipped. Vertices: x y z (float points when
        all three are float, double otherwise); nx ny nz become "Normals";
        red green blue [alpha] become the unsigned char "RGB" or "RGBA"
        colours (floats read as 0..1); u v, s t, texture_u texture_v or
        texture_s texture_t become "TCoords"; every other property becomes a
        point array of its name and type. Faces (vertex_indices or
        vertex_index, any count and index types) become polygons as stored,
        not triangulated (use DEC Prepare Mesh before the DEC filters); faces
        with fewer than 3 vertices are dropped with a warning. Face colours
        give the cell "RGB"/"RGBA" array, other face properties cell arrays of
        their name. "tristrips" elements (-1 starts a new strip), which VTK
        9.2's reader drops, are appended as triangles with the strip's
        alternating orientation; the degenerate turn triangles are dropped;
        the field array "DECNumberOfStripTriangles" counts them and they get 0
        in the faces' cell arrays. A malformed file (counts the file cannot
        hold, negative counts, truncated data, non-numeric values, vertex ids
        out of range, an unsupported format) gives an error naming the
        element, the record and the byte offset or line, and an empty output.
      </Documentation>
      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>
          The PLY file to read (usually ending in .ply).
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="ply"
                       file_description="PLY meshes with triangle strips (DEC)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
