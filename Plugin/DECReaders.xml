<ServerManagerConfiguration>
  <!--
    Readers of the DEC plugin. A reader proxy lives in the "sources" group; its
    ReaderFactory hint registers the file extension with File > Open (and with
    OpenDataFile in pvpython), which then asks the class's CanReadFile.
  -->
  <ProxyGroup name="sources">

    <!-- ================================================================== -->
    <SourceProxy name="DECOFFReader"
                 class="vtkDECOFFReader"
                 label="DEC OFF Reader">
      <Documentation long_help="Read Geomview OFF polygon meshes (.off): polygons as stored, with optional vertex normals, colours and texture coordinates and face colours."
                     short_help="Read OFF polygon meshes.">
        Reads ASCII Object File Format files (Geomview OFF, the format of the
        CGAL, Princeton and libigl mesh collections). The header keyword may be
        OFF, COFF (vertex colours), NOFF (vertex normals), STOFF (texture
        coordinates), any combination of those prefixes, or nOFF with
        dimension 3; 4OFF (homogeneous), other dimensions and OFF BINARY are
        refused with an error. Comments (#) and blank lines may appear
        anywhere, and the counts may stand on the header line. Every face
        with 3 or more vertices becomes one polygon with the vertex ids of
        the file, not triangulated (use DEC Prepare Mesh or Triangulate before
        the DEC filters); faces with fewer vertices are skipped with a
        warning. Points are double precision. Arrays, when the file has that
        data: point "Normals", point "Colors" (unsigned char RGB or RGBA),
        point "TextureCoordinates", cell "Colors" (the optional face colours;
        faces without one get grey 170), cell "ColorMapIndex" (faces with a
        single colour number, -1 elsewhere), and the field array "OFFHeader"
        holding the header keyword. Any malformed file gives an error naming
        the line and what was expected, and an empty output.
      </Documentation>
      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>
          The OFF file to read (usually ending in .off).
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off"
                       file_description="OFF mesh files (Geomview Object File Format)" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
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
