<ServerManagerConfiguration>
  <!-- Being written (issue 3). -->
</ServerManagerConfiguration>
