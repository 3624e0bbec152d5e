<ServerManagerConfiguration>
  <!-- Being written (issue 4). -->
</ServerManagerConfiguration>
