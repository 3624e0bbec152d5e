<ServerManagerConfiguration>
  <!-- DECOFFReader (vtkDECOFFReader). Plugin layout, notes shared by the proxies, conventions: Plugin/README.md. -->
  <ProxyGroup name="sources">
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
  </ProxyGroup>
</ServerManagerConfiguration>
